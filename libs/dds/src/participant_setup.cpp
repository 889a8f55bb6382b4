#include "participant_setup.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace trustalloc::dds::detail {
namespace {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Each UDP socket's receive buffer, as the QoS file's transport has it (config/qos/trustalloc.xml).
constexpr std::uint32_t kReceiveBuffer = 4u << 20;
}  // namespace

std::string default_qos_file() {
  if (const char* env = std::getenv("FASTDDS_DEFAULT_PROFILES_FILE")) return env;
  return TRUSTALLOC_DEFAULT_QOS_FILE;
}

void load_profiles(const std::string& file) {
  static std::mutex mutex;
  static std::vector<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  std::error_code ec;
  const std::string canonical = std::filesystem::weakly_canonical(file, ec).string();
  for (const auto& f : loaded) {
    if (f == canonical) return;
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK && loaded.empty()) {
    throw std::runtime_error("cannot load the DDS QoS profiles in " + file);
  }
  loaded.push_back(canonical);
}

void fast_dds_logs_to_stderr() {
  static std::once_flag once;
  std::call_once(once, [] {
    using eprosima::fastdds::dds::Log;
    auto consumer = std::make_unique<eprosima::fastdds::dds::StdoutErrConsumer>();
    consumer->stderr_threshold(Log::Kind::Info);  // every kind at or above Info: all of them
    Log::ClearConsumers();
    Log::RegisterConsumer(std::move(consumer));
  });
}

void udp_only(fdds::DomainParticipantQos& qos) {
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->receiveBufferSize = kReceiveBuffer;
  qos.transport().user_transports.push_back(udp);
}

void xcdr1_only(fdds::DataWriterQos& qos) {
  qos.representation().m_value = {fdds::XCDR_DATA_REPRESENTATION};
}
void xcdr1_only(fdds::DataReaderQos& qos) {
  qos.type_consistency().representation.m_value = {fdds::XCDR_DATA_REPRESENTATION};
}

}  // namespace trustalloc::dds::detail
