#include "trustalloc/dds/handshake_watch.hpp"

namespace trustalloc::dds {

bool HandshakeWatch::check(Bus& bus, double now, spdlog::logger& log) {
  if (first_ < 0) first_ = since_ = now;
  if (bus.rejoins() >= max_rejoins_ || now - since_ < patience_) return false;
  const std::size_t mine =
      bus.stalled_handshakes(patience_, true);  // peers below us: ours to act on
  const std::size_t any = mine ? mine : bus.stalled_handshakes(2 * patience_, false);
  if (any == 0) return false;
  log.warn(
      "{} DDS Security handshake{} stalled for over {:.0f} s: leaving the domain and joining again "
      "(rejoin {} of at most {})",
      any, any == 1 ? "" : "s", mine ? patience_ : 2 * patience_, bus.rejoins() + 1, max_rejoins_);
  bus.rejoin();
  since_ = now;
  log.info("joined again as participant {}", bus.guid());
  return true;
}

}  // namespace trustalloc::dds
