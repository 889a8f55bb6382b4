# Thin mains. Each service directory is one executable in build/bin/.
add_subdirectory(trustalloc)
