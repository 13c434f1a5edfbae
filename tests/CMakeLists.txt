add_subdirectory(site)
