#include "negotiate_dds.hpp"

#include <stdexcept>

namespace trustalloc::cli {

negotiation::Transcript run_script_over_dds(const negotiation::Script&, int) {
  throw std::runtime_error("the dds transport is not built yet");
}

}  // namespace trustalloc::cli
