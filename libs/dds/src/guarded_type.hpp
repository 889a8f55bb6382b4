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
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

namespace trustalloc::dds::detail {

/// Set by Guarded::deserialize on this thread when a sample did not decode.
inline thread_local bool undecodable_sample = false;

/// Whether the last deserialize() on this thread failed; clears the mark.
inline bool take_undecodable_mark() {
  const bool was = undecodable_sample;
  undecodable_sample = false;
  return was;
}

/// Takes every sample `reader` holds, one by one into `sample` (a reader over a Guarded type):
/// `undecodable(writer)` for each that did not decode, with its writer's GUID, `valid(info)` for
/// each valid one; dropped either way, and the reader reads on.
template <typename Msg, typename Undecodable, typename Valid>
void take_each(eprosima::fastdds::dds::DataReader* reader, Msg& sample, Undecodable undecodable,
               Valid valid) {
  using eprosima::fastrtps::types::ReturnCode_t;
  eprosima::fastdds::dds::SampleInfo info;
  for (;;) {
    // Who sent the next sample, asked before taking it: Fast DDS 2.9 answers NO_DATA without
    // an info for a sample that did not decode (and has dropped it from the history).
    eprosima::fastdds::dds::SampleInfo next;
    if (reader->get_first_untaken_info(&next) != ReturnCode_t::RETCODE_OK) break;
    take_undecodable_mark();
    const auto rc = reader->take_next_sample(&sample, &info);
    if (take_undecodable_mark()) {
      undecodable(next.sample_identity.writer_guid());
      continue;
    }
    if (rc != ReturnCode_t::RETCODE_OK) break;
    if (info.valid_data) valid(info);
  }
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
