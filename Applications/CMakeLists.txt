add_subdirectory(geosketch)
