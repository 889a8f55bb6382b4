// Writes the binary seed corpora: corpus/fuzz_samples (one valid sample of every IDL type,
// serialised by the generated code, in both byte orders, plus a few variants) and
// corpus/fuzz_negotiation (negotiations in the input format of negotiation_input.hpp).
//   build-fuzz/bin/fuzz_make_seeds tests/fuzz/corpus
// Run again when idl/trustalloc.idl or negotiation_input.hpp changes; the YAML corpora are copies
// of config/scenarios/*.yaml, tests/negotiation/*.yaml and a few hand-written files.
#include "negotiation_input.hpp"
#include "samples.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastrtps/rtps/common/SerializedPayload.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace trustalloc;
using namespace trustalloc::fuzz;
using eprosima::fastrtps::rtps::SerializedPayload_t;
namespace fs = std::filesystem;

namespace {

fs::path out_dir;

void write(const fs::path& dir, const std::string& name, const std::vector<std::uint8_t>& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

template <typename Msg, typename PubSub>
void sample_seeds(Type type, int variants) {
  PubSub pubsub;
  for (int variant = 0; variant < variants; ++variant) {
    Msg sample;
    valid_sample(sample, variant);
    const std::uint32_t size = pubsub.getSerializedSizeProvider(&sample)();
    for (bool big : {false, true}) {
      SerializedPayload_t payload(size);
      eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.max_size);
      eprosima::fastcdr::Cdr cdr(
          buffer,
          big ? eprosima::fastcdr::Cdr::BIG_ENDIANNESS : eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
          eprosima::fastcdr::Cdr::DDS_CDR);
      cdr.serialize_encapsulation();
      sample.serialize(cdr);
      payload.length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
      if (!big) {  // the generated serialize() gives the same bytes
        SerializedPayload_t check(size);
        if (!pubsub.serialize(&sample, &check) || check.length != payload.length ||
            std::memcmp(check.data, payload.data, payload.length) != 0) {
          std::cerr << "serialize() differs for " << name_of(type) << "\n";
          std::exit(1);
        }
      }
      const auto selector = static_cast<std::uint8_t>(type);
      std::vector<std::uint8_t> bytes{selector};
      bytes.insert(bytes.end(), payload.data, payload.data + payload.length);
      char name[96];
      std::snprintf(name, sizeof name, "%02d-%s-%d-%s.cdr", static_cast<int>(type), name_of(type),
                    variant, big ? "be" : "le");
      write(out_dir / "fuzz_samples", name, bytes);
      if (variant == 0 && !big) {
        // A truncated payload read into a sample that still holds a valid one (bit 7).
        std::vector<std::uint8_t> cut{static_cast<std::uint8_t>(selector | 0x80)};
        cut.insert(cut.end(), payload.data, payload.data + payload.length / 2);
        std::snprintf(name, sizeof name, "%02d-%s-truncated-prefilled.cdr", static_cast<int>(type),
                      name_of(type));
        write(out_dir / "fuzz_samples", name, cut);
      }
    }
  }
}

// --- negotiation inputs --------------------------------------------------------------------

using namespace trustalloc::fuzz::negotiation_input;

// An input in the format of negotiation_input.hpp, part by part.
struct NegotiationSeed {
  std::vector<std::uint8_t> bytes;
  int n;
  std::vector<int> parties;

  NegotiationSeed(int members, unsigned party_mask, unsigned human_mask, bool evidence,
                  int drop_after, int max_rounds, int timeout_ms, int deadline_ms,
                  std::vector<int> assigned = {})
      : n(members) {
    for (int a = 0; a < n; ++a) {
      if (party_mask & (1u << a)) parties.push_back(a);
    }
    put({n - 2, static_cast<int>(party_mask), static_cast<int>(human_mask),
         (evidence ? 1 : 0) | ((drop_after - 1) << 1) | ((max_rounds - 1) << 3),
         timeout_ms / 10 - 1, deadline_ms / 20 - 1, 0});
    assigned.resize(n, 0);
    for (int a : assigned) put({a});
  }
  void put(std::initializer_list<int> values) {
    for (int v : values) bytes.push_back(static_cast<std::uint8_t>(v));
  }
  // Predictions (values as Bytes::value(): b < 160 is b / 159), honest utilities (b / 255),
  // evidence.
  NegotiationSeed& players(const std::vector<std::vector<int>>& predicted,
                           const std::vector<std::vector<int>>& utilities,
                           const std::vector<std::vector<std::array<int, 3>>>& evidence = {},
                           int start = 0) {
    unsigned mask = 0;
    for (std::size_t k = 0; k < predicted.size(); ++k) mask |= predicted[k].empty() ? 0u : 1u << k;
    put({static_cast<int>(mask)});
    for (const auto& p : predicted) {
      if (p.empty()) continue;
      put({0});  // size byte < kOddSize: n values
      for (int v : p) put({v});
    }
    for (const auto& u : utilities) {
      for (int v : u) put({v});
    }
    mask = 0;
    for (std::size_t k = 0; k < evidence.size(); ++k) mask |= evidence[k].empty() ? 0u : 1u << k;
    put({static_cast<int>(mask)});
    for (const auto& e : evidence) {
      for (const auto& c : e) put({c[0], c[1], c[2]});
    }
    put({start});
    return *this;
  }
  NegotiationSeed& honest_round() {
    for (std::size_t k = 0; k < parties.size(); ++k) put({kHonest, static_cast<int>(k)});
    return *this;
  }
  NegotiationSeed& ops(std::initializer_list<int> values) {
    put(values);
    return *this;
  }
};

void negotiation_seeds() {
  const fs::path dir = out_dir / "fuzz_negotiation";
  {  // Two robots, Zeuthen: a0 concedes to a1 in round 2 (as tests/unit/negotiation_test.cpp).
    NegotiationSeed s(2, 0b11, 0, false, 2, 6, 50, 1000);
    s.players({}, {{204, 127}, {76, 153}})
        .honest_round()
        .honest_round()
        .honest_round()
        .ops({kTick, 10});
    write(dir, "two-party-concession.bin", s.bytes);
  }
  {  // Three camps, evidence strategy; party 0 shares evidence in round 1, the others re-evaluate.
    NegotiationSeed s(3, 0b111, 0, true, 2, 8, 50, 1000);
    s.players({}, {{230, 127, 25}, {51, 230, 153}, {25, 127, 230}},
              {{{200, 100, 40}, {10, 60, 40}, {30, 50, 40}}});
    for (int round = 0; round < 5; ++round) s.honest_round();
    write(dir, "evidence-three-camps.bin", s.bytes);
  }
  {  // A human who refuses; a robot who tries to refuse; a malformed message; a party lost.
    NegotiationSeed s(4, 0b1111, 0b0011, false, 2, 6, 50, 1000, {1, 0, 2, 0});
    s.players({}, {{230, 20, 100, 90}, {200, 60, 150, 40}, {240, 30, 30, 200}, {250, 10, 180, 20}});
    s.ops({kHonest, 0x80, kHonest, 0x83, kHonest, 1, kHonest, 2, kMalformed, 1, kHonest, 3});
    s.ops({kLost, 2}).honest_round().honest_round().ops({kTick, 30, kSameTick});
    write(dir, "refusal-and-loss.bin", s.bytes);
  }
  {  // A silent party (2) is missed, then dropped; the others agree.
    NegotiationSeed s(3, 0b111, 0, false, 2, 8, 50, 2000);
    s.players({}, {{200, 100, 20}, {150, 180, 20}, {10, 10, 250}});
    for (int round = 0; round < 4; ++round) s.ops({kHonest, 0, kHonest, 1, kTick, 30});
    write(dir, "silent-party.bin", s.bytes);
  }
  {  // Nobody answers in time: the deadline decides by the fallback, with the predictions.
    NegotiationSeed s(5, 0b10110, 0b00100, false, 3, 16, 200, 300, {3, 1, 0, 2, 4});
    s.players({{10, 80, 150, 60, 30}, {100, 90, 120, 40, 70}, {}},
              {{20, 40, 60, 80, 100}, {100, 80, 60, 40, 20}, {50, 50, 50, 50, 50}}, {}, 10);
    s.ops({kTick, 50, kHonest, 1, kTick, 60, kHonest, 2, kTick, 0});
    write(dir, "deadline-fallback.bin", s.bytes);
  }
  {  // Hostile replies: fields out of range one by one, then duplicate, resent and old-round
     // replies.
    NegotiationSeed s(3, 0b111, 0b001, false, 2, 6, 50, 1000);
    s.players({}, {{200, 100, 20}, {150, 180, 20}, {10, 10, 250}});
    // kHostile: flags, round, party, proposal, utilities size, values..., [evidence ...]
    s.ops({kHostile, 0, 0, 0, 1, 0, 100, 171, 50});   // a NaN utility
    s.ops({kHostile, 2, 0, 1, 1, 0, 100, 50, 50});    // for another task
    s.ops({kHostile, 0, 3, 2, 1, 0, 100, 50, 50});    // a round not yet called
    s.ops({kHostile, 0, 0, 201, 1, 0, 100, 50, 50});  // not a party
    s.ops({kHostile, 0, 0, 0, 250, 0, 100, 50, 50});  // an unknown candidate
    s.ops({kHostile, 0, 0, 1, 1, 222, 100, 50});      // too few utilities
    s.ops({kHostile, 8, 0, 2, 2, 0, 10, 20, 30,       // evidence: 3 beliefs, 3 counts
           0,        1, 2, 3, 4, 0, 11, 12, 13, 14, 0, 15, 16, 17, 18, 0, 1, 2, 3});
    s.ops({kHonest, 0, kHonest, 1, kResend, kHonest, 2, kOldCall, 0, 0, kTick, 30, kResend});
    s.ops({kHostile, 4, 0, 0, 0, 0, 1, 2, 3});  // a refusal by the human
    write(dir, "hostile-replies.bin", s.bytes);
  }
  {  // Eight members, six parties, rounds of honest play with concessions.
    NegotiationSeed s(8, 0b11111100, 0b10000001, false, 2, 16, 100, 5120, {0, 1, 2, 3, 4, 0, 1, 2});
    std::vector<std::vector<int>> u(6, std::vector<int>(8));
    for (int k = 0; k < 6; ++k) {
      for (int c = 0; c < 8; ++c) u[k][c] = (k * 37 + c * 53 + 11) % 256;
    }
    s.players({}, u);
    for (int round = 0; round < 10; ++round) s.honest_round();
    write(dir, "eight-members.bin", s.bytes);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds CORPUS_DIR   (e.g. tests/fuzz/corpus)\n";
    return 2;
  }
  out_dir = argv[1];
  sample_seeds<msg::TaskRequest, msg::TaskRequestPubSubType>(Type::TaskRequest, 1);
  sample_seeds<msg::TaskAnnouncement, msg::TaskAnnouncementPubSubType>(Type::TaskAnnouncement, 1);
  sample_seeds<msg::Preference, msg::PreferencePubSubType>(Type::Preference, 1);
  sample_seeds<msg::AssignmentBatch, msg::AssignmentBatchPubSubType>(Type::AssignmentBatch, 1);
  sample_seeds<msg::OutcomeBatch, msg::OutcomeBatchPubSubType>(Type::OutcomeBatch, 1);
  sample_seeds<msg::BeliefUpdate, msg::BeliefUpdatePubSubType>(Type::BeliefSnapshot, 1);
  sample_seeds<msg::AgentStatus, msg::AgentStatusPubSubType>(Type::AgentStatus, 1);
  sample_seeds<msg::CoordinatorStatus, msg::CoordinatorStatusPubSubType>(Type::CoordinatorStatus,
                                                                         1);
  sample_seeds<msg::NegotiationCall, msg::NegotiationCallPubSubType>(Type::NegotiationCall, 2);
  sample_seeds<msg::NegotiationReply, msg::NegotiationReplyPubSubType>(Type::NegotiationReply, 3);
  sample_seeds<msg::NegotiationTranscript, msg::NegotiationTranscriptPubSubType>(
      Type::NegotiationTranscript, 1);
  sample_seeds<msg::ResultBatch, msg::ResultBatchPubSubType>(Type::ResultBatch, 1);
  negotiation_seeds();
  std::cout << "seeds written under " << out_dir << "\n";
  return 0;
}
