#pragma once
// Type support that survives bytes which do not decode.
//
// Fast CDR throws on a sample it cannot decode (an encapsulation header it does not know, a
// length past the end of the payload). The generated `<Type>PubSubType::deserialize` catches
// only NotEnoughMemoryException; anything else escapes `DataReader::take_next_sample()` and ends
// the process (finding F1 in tests/fuzz/README.md). `Guarded<PubSub>` is the generated type
// support with a deserialize() that catches every exception, leaves a default-constructed sample
// and marks the failure for the calling thread; the reader's listener (bus.cpp) takes that mark
// and drops, counts and logs the sample with its sender like any other malformed one.
//
// Everything else (type name, key, size bounds, is_bounded/is_plain, hence data sharing) is the
// generated class's own: Guarded only overrides deserialize().

#include <fastdds/rtps/common/SerializedPayload.h>

namespace trustalloc::dds::detail {

/// Set by Guarded::deserialize on this thread when a sample did not decode.
inline thread_local bool undecodable_sample = false;

/// Whether the last deserialize() on this thread failed; clears the mark.
inline bool take_undecodable_mark() {
  const bool was = undecodable_sample;
  undecodable_sample = false;
  return was;
}

template <typename PubSub>
class Guarded final : public PubSub {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (PubSub::deserialize(payload, data)) return true;
    } catch (...) {
      // Fast CDR's BadParamException, std::bad_alloc, ...: the sample is dropped below.
    }
    *static_cast<typename PubSub::type*>(data) = typename PubSub::type{};
    undecodable_sample = true;
    return false;
  }
};

}  // namespace trustalloc::dds::detail
