# Durable state in an embedded SQLite database: what an agent learned, so that a restarted
# process resumes exactly where it was. Schema: docs/reliability.md.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(trustalloc_store src/agent_store.cpp src/ledger_store.cpp src/sqlite.cpp)
add_library(trustalloc::store ALIAS trustalloc_store)
target_include_directories(trustalloc_store PUBLIC include PRIVATE src)
target_link_libraries(trustalloc_store PUBLIC trustalloc::core PRIVATE PkgConfig::SQLITE3 trustalloc_warnings)
