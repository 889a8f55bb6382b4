# The only code that sees Fast DDS or IDL-generated types, and the DDS Security set-up: the
# checks of a participant's credentials, and the making of a team's (issue_credentials.hpp, with
# the openssl command run through libs/launch, which has no DDS).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Types generated at build time into the build tree only: `target`, a static library of the
# C++ that fastddsgen makes of `idl` (named `stem`.idl) in `out`.
function(trustalloc_idl_library target idl stem out)
  set(sources ${out}/${stem}.cxx ${out}/${stem}PubSubTypes.cxx)
  file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${idl})
  add_custom_command(
    OUTPUT ${sources} ${out}/${stem}.h ${out}/${stem}PubSubTypes.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${FASTDDSGEN} -replace -d ${out} ${idl} > ${out}/fastddsgen.log
    DEPENDS ${idl}
    COMMENT "fastddsgen ${shown}"
    VERBATIM)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${out})
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
  target_compile_options(${target} PRIVATE -w)  # generated code: not ours to fix
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# The team's topics.
trustalloc_idl_library(trustalloc_idl ${PROJECT_SOURCE_DIR}/idl/trustalloc.idl trustalloc
                       ${CMAKE_CURRENT_BINARY_DIR}/idl)
# The ROS 2 face of the team (ros_bridge.hpp): the types of the rt/trustalloc/... topics.
trustalloc_idl_library(trustalloc_ros2_idl ${PROJECT_SOURCE_DIR}/idl/ros2/trustalloc_msgs.idl
                       trustalloc_msgs ${CMAKE_CURRENT_BINARY_DIR}/idl_ros2)

add_library(trustalloc_dds
  src/bus.cpp
  src/convert.cpp
  src/convert_negotiation.cpp
  src/ping.cpp
  src/security.cpp
  src/credentials.cpp
  src/handshake_watch.cpp
  src/issue_credentials.cpp
  src/participant_setup.cpp
  src/bridge_logic.cpp
  src/ros_bridge.cpp
)
add_library(trustalloc::dds ALIAS trustalloc_dds)
target_include_directories(trustalloc_dds PUBLIC include)
target_compile_definitions(trustalloc_dds PRIVATE
  TRUSTALLOC_DEFAULT_QOS_FILE="${PROJECT_SOURCE_DIR}/config/qos/trustalloc.xml")
find_package(OpenSSL REQUIRED)  # the checks of DDS Security credentials (src/credentials.cpp)
find_package(spdlog REQUIRED)   # HandshakeWatch logs its rejoins to the caller's logger
find_package(fmt REQUIRED)      # the documents of src/issue_credentials.cpp
target_link_libraries(trustalloc_dds PUBLIC trustalloc::core spdlog::spdlog PRIVATE trustalloc_idl trustalloc_ros2_idl fastrtps
                                      OpenSSL::Crypto trustalloc::launch fmt::fmt trustalloc_warnings)
