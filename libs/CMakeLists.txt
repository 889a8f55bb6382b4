# Dependencies point one way: core ← config, core ← report; services use them all.
add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(report)
