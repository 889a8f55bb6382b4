#pragma once
// How fuzz_negotiation reads its input (shared with make_seeds.cpp, which writes the seeds).
// Bytes are read front to back; past the end every byte reads as 0.
//
// Header, one byte each unless said otherwise:
//   team size n = 2 + b % 7 (2..8)
//   party mask (bit i: member i is a party; fewer than two parties: every member is one)
//   human mask (bit i: member i is a human)
//   settings: bit 0 strategy (0 zeuthen, 1 evidence); bits 1-2: drop_after = 1 + v % 3;
//             bits 3-6: max_rounds = 1 + v (1..16)
//   round_timeout = 0.01 * (1 + b % 64) s
//   deadline = 0.02 * (1 + b) s
//   tolerance = 0.05 * (b % 8)
//   n bytes: tasks assigned so far, b % 5 per member
//   predicted mask (bit k: the k-th party has a prediction), then per such party a size byte
//     (b < kOddSize: n, else b % (n + 2)) and that many Bytes::value() (non-finite ones read as 0)
//   per party, n bytes: its honest utilities, b / 255
//   evidence mask (bit k: the k-th party shares evidence), then per such party and member three
//     bytes: lower = b1 / 255, upper = lower + (1 - lower) * b2 / 255 (both dimensions),
//     observations = b3
//   start time = 0.01 * b s
// Then operations until the input ends (at most kMaxOps); the operation is the byte % 16.

#include <cstddef>
#include <cstdint>

namespace trustalloc::fuzz::negotiation_input {

enum Op : std::uint8_t {
  kHonest = 0,   // 0..4: party (next byte % parties) answers the latest call as its strategy says;
                 //       bit 7 of that byte: a refusal instead
  kHostile = 5,  // 5..7: a reply with arbitrary fields (hostile_reply() in fuzz_negotiation.cpp)
  kTick = 8,     // 8, 9: time passes by (next byte) * 2 ms, then on_tick
  kLongTick = 10,   // time passes by (next byte) * 50 ms, then on_tick
  kResend = 11,     // the last reply sent, again
  kLost = 12,       // on_party_lost(next byte % (n + 2))
  kMalformed = 13,  // on_malformed(next byte < 128 ? member byte % n : nobody)
  kOldCall = 14,    // party (next byte) answers an earlier call (next byte % calls so far)
  kSameTick = 15,   // on_tick without time passing
};

inline constexpr int kMaxOps = 400;
inline constexpr std::uint8_t kOddSize = 200;  // size bytes from here on give other sizes than n

}  // namespace trustalloc::fuzz::negotiation_input
