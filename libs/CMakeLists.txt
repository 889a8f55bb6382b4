# Dependencies point one way: core ← config, core ← report, core ← dds, core ← store ← node,
# config + report ← launch (no DDS), dds + launch ← bench; services use them all.
add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(report)
add_subdirectory(dds)
add_subdirectory(store)
add_subdirectory(node)
add_subdirectory(launch)
add_subdirectory(bench)
