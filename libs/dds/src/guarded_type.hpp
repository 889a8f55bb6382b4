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
// A sample that does not decode is left holding its leading members, the rest default: that is
// how an unregistration carrying only its key (below) finds its instance.
//
// Small keys get another instance handle (getKey, below).
//
// Everything else (type name, size bounds, is_bounded/is_plain, hence data sharing) is the
// generated class's own: Guarded overrides deserialize() and getKey() only.

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

namespace trustalloc::dds::detail {

/// Set by Guarded::deserialize on this thread when a sample did not decode.
inline thread_local bool undecodable_sample = false;

/// Whether the last deserialize() on this thread failed; clears the mark.
inline bool take_undecodable_mark() {
  const bool was = undecodable_sample;
  undecodable_sample = false;
  return was;
}

/// The order in which samples taken together reached the reader, as indexes into `infos`: each
/// writer's samples by sequence number, the writers interleaved by reception time.
///
/// Fast DDS 2.9 takes a keyed reader's samples instance by instance, in the order of the instance
/// handles (DataReaderImpl::read_or_take_next_sample asks the history for its first instance
/// with data), not in the order they came. A coordinator that fell behind by a few task requests
/// decided them in the order of their keys' bytes; this puts them back in order.
inline std::vector<std::size_t> arrival_order(
    const std::vector<eprosima::fastdds::dds::SampleInfo>& infos) {
  using eprosima::fastrtps::rtps::GUID_t;
  // Each writer's samples, by sequence number (a repair that came late keeps its place).
  std::vector<std::vector<std::size_t>> writers;
  std::vector<GUID_t> guids;
  for (std::size_t i = 0; i < infos.size(); ++i) {
    const GUID_t& g = infos[i].sample_identity.writer_guid();
    const auto w =
        static_cast<std::size_t>(std::find(guids.begin(), guids.end(), g) - guids.begin());
    if (w == guids.size()) {
      guids.push_back(g);
      writers.emplace_back();
    }
    writers[w].push_back(i);
  }
  for (auto& w : writers)
    std::stable_sort(w.begin(), w.end(), [&](std::size_t a, std::size_t b) {
      return infos[a].sample_identity.sequence_number() <
             infos[b].sample_identity.sequence_number();
    });
  // Merged: the writer whose next sample was received first goes next.
  std::vector<std::size_t> order, next(writers.size(), 0);
  order.reserve(infos.size());
  while (order.size() < infos.size()) {
    std::size_t best = writers.size();
    for (std::size_t w = 0; w < writers.size(); ++w) {
      if (next[w] == writers[w].size()) continue;
      if (best == writers.size() || infos[writers[w][next[w]]].reception_timestamp <
                                        infos[writers[best][next[best]]].reception_timestamp)
        best = w;
    }
    order.push_back(writers[best][next[best]++]);
  }
  return order;
}

/// Takes every sample `reader` holds into `Msg`s (a reader over a Guarded type):
/// `undecodable(writer)` for each that did not decode, with its writer's GUID, then
/// `valid(sample, info)` for each valid one in the order they arrived; dropped either way, and
/// the reader reads on. A keyless reader's history is one instance, already in that order: its
/// samples go on as they are taken. A keyed reader's backlog is taken whole and put in order
/// (arrival_order).
template <typename Msg, typename Undecodable, typename Valid>
void take_each(eprosima::fastdds::dds::DataReader* reader, Undecodable undecodable, Valid valid) {
  using eprosima::fastrtps::types::ReturnCode_t;
  const bool keyed = reader->type()->m_isGetKeyDefined;
  std::vector<Msg> samples;
  std::vector<eprosima::fastdds::dds::SampleInfo> infos;
  for (;;) {
    // Who sent the next sample, asked before taking it: Fast DDS 2.9 answers NO_DATA without
    // an info for a sample that did not decode (and has dropped it from the history).
    eprosima::fastdds::dds::SampleInfo next, info;
    if (reader->get_first_untaken_info(&next) != ReturnCode_t::RETCODE_OK) break;
    take_undecodable_mark();
    Msg sample;
    const auto rc = reader->take_next_sample(&sample, &info);
    if (take_undecodable_mark()) {
      undecodable(next.sample_identity.writer_guid());
      continue;
    }
    if (rc != ReturnCode_t::RETCODE_OK) break;
    if (!info.valid_data) continue;
    if (!keyed) {
      valid(sample, info);
      continue;
    }
    samples.push_back(std::move(sample));
    infos.push_back(info);
  }
  if (samples.size() == 1) return valid(samples[0], infos[0]);
  for (const std::size_t i : arrival_order(infos)) valid(samples[i], infos[i]);
}

template <typename PubSub>
class Guarded final : public PubSub {
 public:
  // A key whose key-only payload (encapsulation and key) fits 16 bytes gets those bytes, little
  // endian, as its instance handle, not the specification's big-endian key hash: that is the
  // handle a Fast DDS 2.9.1 reader gives an unregistration or disposal that carries the key alone
  // (MessageReceiver::proc_Submsg_Data copies such a payload as it is), which is what Cyclone DDS
  // sends. With the key hash, a Cyclone client's unregistration of a task landed on an instance
  // of its own and the task's stayed alive in the coordinator's reader for good. Fast DDS writers
  // send the handle with every sample (PID_KEY_HASH), so every writer's samples of one key share
  // one instance. Larger keys keep the generated MD5 hash (a larger payload is decoded instead).
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override {
    using Msg = typename PubSub::type;
    constexpr std::size_t kEncapsulation = 4, kHandle = 16;
    if (force_md5 || !this->m_isGetKeyDefined ||
        kEncapsulation + Msg::getKeyMaxCdrSerializedSize() > kHandle)
      return PubSub::getKey(data, handle, force_md5);
    char bytes[kHandle] = {};
    eprosima::fastcdr::FastBuffer buffer(bytes, sizeof bytes);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.serialize_encapsulation();
    static_cast<Msg*>(data)->serializeKey(cdr);
    std::memcpy(handle->value, bytes, kHandle);
    return true;
  }

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (PubSub::deserialize(payload, data)) return true;
    } catch (...) {
      // Fast CDR's BadParamException, std::bad_alloc, ...: the sample is dropped below.
    }
    // Decoded again into a blank sample, keeping what decodes: the leading members. Fast DDS
    // also calls deserialize() to find the instance of an unregistration or disposal sent
    // without a key hash (Cyclone DDS sends none to a reader that does not ask for one), whose
    // payload is the serialized key alone; every keyed type of the project declares its key
    // members first, so they are what decodes, and the instance found is the right one.
    auto* sample = static_cast<typename PubSub::type*>(data);
    *sample = typename PubSub::type{};
    try {
      PubSub::deserialize(payload, data);
    } catch (...) {
    }
    undecodable_sample = true;
    return false;
  }
};

}  // namespace trustalloc::dds::detail
