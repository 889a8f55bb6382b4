# Dependencies point one way: core ← config, core ← report, core ← store ← node,
# config + report ← launch (no DDS), core + launch ← dds (it runs openssl through launch to make
# a team's credentials), dds + launch ← bench; services use them all.
add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(report)
add_subdirectory(launch)
add_subdirectory(dds)
add_subdirectory(store)
add_subdirectory(node)
add_subdirectory(bench)
