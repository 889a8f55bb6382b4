#pragma once
// A peer (buggy, or hostile) whose writer has the right type name but sends whatever bytes it
// likes: the undecodable-sample tests of the bus and of the ROS 2 bridge.

#include "bus_fixture.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace trustalloc::test {

namespace fdds = eprosima::fastdds::dds;
using Bytes = std::vector<std::uint8_t>;
using eprosima::fastrtps::types::ReturnCode_t;

/// A type support that writes the bytes it is given as the serialized payload (encapsulation
/// header included), under another type's name and keyed like it, so that it matches its readers.
class RawBytesType : public fdds::TopicDataType {
 public:
  RawBytesType(const std::string& name, bool keyed) {
    setName(name.c_str());
    m_typeSize = 64 * 1024;
    m_isGetKeyDefined = keyed;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<const Bytes*>(data);
    if (bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<std::uint32_t>(static_cast<const Bytes*>(data)->size());
    return [size] { return size; };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool) override {
    if (!m_isGetKeyDefined) return false;
    *handle = eprosima::fastrtps::rtps::InstanceHandle_t{};
    handle->value[0] = 1;  // every raw sample is one instance
    return true;
  }
};

/// One participant with one raw writer on a bus topic.
class RawBytesWriter {
 public:
  /// On bus topic `topic`, with its writer profile.
  RawBytesWriter(int domain, dds::Topic topic, const std::string& type_name, bool keyed)
      : RawBytesWriter(domain, dds::topic_name(topic), type_name, keyed, nullptr) {}
  /// On any topic, with `qos` (the bus's profile of the topic when null).
  RawBytesWriter(int domain, const std::string& name, const std::string& type_name, bool keyed,
                 const fdds::DataWriterQos* qos) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(qos_file()) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load " + qos_file());
    }
    participant_ = factory->create_participant_with_profile(domain, "trustalloc.participant");
    if (!participant_) throw std::runtime_error("cannot create the raw participant");
    fdds::TypeSupport type(new RawBytesType(type_name, keyed));
    type.register_type(participant_);
    auto* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
    auto* publisher = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (!t || !publisher) throw std::runtime_error("cannot create the raw topic/publisher");
    writer_ = qos ? publisher->create_datawriter(t, *qos)
                  : publisher->create_datawriter_with_profile(t, name.substr(name.find('/') + 1));
    if (!writer_) throw std::runtime_error("cannot create the raw writer");
  }
  ~RawBytesWriter() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  RawBytesWriter(const RawBytesWriter&) = delete;
  RawBytesWriter& operator=(const RawBytesWriter&) = delete;

  bool write(Bytes bytes) { return writer_->write(&bytes); }
  bool matched() const {
    fdds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count >= 1;
  }
  std::string guid() const { return to_text(writer_->guid()); }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
};

/// The CDR bytes of a generated sample, as its own type support writes them.
template <typename PubSub, typename Msg>
Bytes encoded(Msg sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) throw std::runtime_error("cannot serialize");
  return Bytes(payload.data, payload.data + payload.length);
}

}  // namespace trustalloc::test
