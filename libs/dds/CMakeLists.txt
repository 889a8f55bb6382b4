# The only code that sees Fast DDS or IDL-generated types, and the DDS Security set-up: the
# checks of a participant's credentials, and the making of a team's (issue_credentials.hpp, with
# the openssl command run through libs/launch, which has no DDS).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Types generated at build time into the build tree only.
set(IDL_FILE ${PROJECT_SOURCE_DIR}/idl/trustalloc.idl)
set(IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/idl)
set(IDL_SOURCES ${IDL_OUT}/trustalloc.cxx ${IDL_OUT}/trustallocPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${IDL_SOURCES} ${IDL_OUT}/trustalloc.h ${IDL_OUT}/trustallocPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${IDL_OUT}
  COMMAND ${FASTDDSGEN} -replace -d ${IDL_OUT} ${IDL_FILE} > ${IDL_OUT}/fastddsgen.log
  DEPENDS ${IDL_FILE}
  COMMENT "fastddsgen idl/trustalloc.idl"
  VERBATIM)
add_library(trustalloc_idl STATIC ${IDL_SOURCES})
target_include_directories(trustalloc_idl PUBLIC ${IDL_OUT})
target_link_libraries(trustalloc_idl PUBLIC fastrtps fastcdr)
target_compile_options(trustalloc_idl PRIVATE -w)  # generated code: not ours to fix
set_target_properties(trustalloc_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(trustalloc_dds
  src/bus.cpp
  src/convert.cpp
  src/convert_negotiation.cpp
  src/ping.cpp
  src/security.cpp
  src/credentials.cpp
  src/handshake_watch.cpp
  src/issue_credentials.cpp
)
add_library(trustalloc::dds ALIAS trustalloc_dds)
target_include_directories(trustalloc_dds PUBLIC include)
target_compile_definitions(trustalloc_dds PRIVATE
  TRUSTALLOC_DEFAULT_QOS_FILE="${PROJECT_SOURCE_DIR}/config/qos/trustalloc.xml")
find_package(OpenSSL REQUIRED)  # the checks of DDS Security credentials (src/credentials.cpp)
find_package(spdlog REQUIRED)   # HandshakeWatch logs its rejoins to the caller's logger
find_package(fmt REQUIRED)      # the documents of src/issue_credentials.cpp
target_link_libraries(trustalloc_dds PUBLIC trustalloc::core spdlog::spdlog PRIVATE trustalloc_idl fastrtps
                                      OpenSSL::Crypto trustalloc::launch fmt::fmt trustalloc_warnings)
