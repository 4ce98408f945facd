# geosketch_add_kernel(<Name> SOURCES ... HEADERS ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# A kernel library (plain C++, no VTK): target GeoSketch<Name>Kernel with the
# alias GeoSketch::<Name>Kernel, its folder as include directory, installed
# with its headers into include/geosketch.
function (geosketch_add_kernel name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;HEADERS;PUBLIC_LINK;PRIVATE_LINK")
  set(target GeoSketch${name}Kernel)
  add_library(${target} ${arg_SOURCES})
  add_library(GeoSketch::${name}Kernel ALIAS ${target})
  # Exported (installed, and for the ParaView plugin's build from the build
  # tree) as GeoSketch::<Name>Kernel, the name the VTK modules link.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name}Kernel)
  set_property(GLOBAL APPEND PROPERTY GEOSKETCH_KERNEL_TARGETS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/geosketch>)
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC_LINK} PRIVATE ${arg_PRIVATE_LINK})
  install(TARGETS ${target} EXPORT GeoSketch
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${arg_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/geosketch)
endfunction ()
