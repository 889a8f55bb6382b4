# Dependencies point one way: core ← config, core ← report, core ← dds; services use them all.
add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(report)
add_subdirectory(dds)
