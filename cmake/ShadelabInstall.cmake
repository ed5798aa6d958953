# cmake --install: the binary, the public headers, and a CMake package so that another project can
#   find_package(shadelab CONFIG REQUIRED)  and  target_link_libraries(app PRIVATE shadelab::shadelab)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(modules GLOBAL PROPERTY SHADELAB_MODULES)
install(TARGETS shadelab_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS shadelab ${modules} EXPORT shadelabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/shadelab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The scene library (scenes/lecture/...), found by the binary at BIN/../share/shadelab/scenes.
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadelab/scenes)
install(EXPORT shadelabTargets NAMESPACE shadelab:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadelab)
configure_package_config_file(cmake/shadelabConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/shadelabConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadelab)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/shadelabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/shadelabConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/shadelabConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadelab)
