#pragma once
// What every participant of this library is set up with, whichever topics it carries: the
// team's Bus (bus.cpp) and the ROS 2 side of the bridge (ros_bridge.cpp).

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <string>

namespace trustalloc::dds::detail {

/// FASTDDS_DEFAULT_PROFILES_FILE, else the installed config/qos/trustalloc.xml.
std::string default_qos_file();

/// Profiles are process-wide in Fast DDS: loads each file once. A second file can only add
/// profiles under new names, so the first file loaded stays in force for names both define.
/// Throws std::runtime_error when the first file cannot be loaded.
void load_profiles(const std::string& file);

/// Fast DDS logs its errors and warnings on standard output by default, where a command's result
/// goes (`bench e2e --json` printed security errors in the middle of its JSON): every entry goes
/// to standard error instead, once per process.
void fast_dds_logs_to_stderr();

/// UDPv4 only, instead of the QoS file's transports (not beside them), each socket's receive
/// buffer as the QoS file's transport has it (Transport::Udp).
void udp_only(eprosima::fastdds::dds::DomainParticipantQos& qos);

/// Every writer and reader announces XCDR1, the only representation Fast CDR 2.9 writes and
/// reads, so that a foreign DDS refuses to match an XCDR2-only endpoint of its own (and reports it
/// there). Fast DDS 2.9.1 itself never compares representations when matching
/// (EDP::checkDataRepresentationQos is not called), and its XML profiles have no element for it.
void xcdr1_only(eprosima::fastdds::dds::DataWriterQos& qos);
void xcdr1_only(eprosima::fastdds::dds::DataReaderQos& qos);  ///< @copydoc xcdr1_only

}  // namespace trustalloc::dds::detail
