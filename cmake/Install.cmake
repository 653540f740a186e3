# Install rules, the exported package (find_package(antumbra CONFIG) links
# antumbra::antumbra) and a pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS antumbra EXPORT antumbraTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/antumbra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT antumbraTargets
    NAMESPACE antumbra::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/antumbra)

configure_package_config_file(cmake/antumbraConfig.cmake.in
    ${PROJECT_BINARY_DIR}/antumbraConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/antumbra
    PATH_VARS ANTUMBRA_INSTALL_PLUGIN_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/antumbraConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/antumbraConfig.cmake ${PROJECT_BINARY_DIR}/antumbraConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/antumbra)

# The way from <libdir>/pkgconfig back up to the prefix, independent of the prefix itself.
file(RELATIVE_PATH ANTUMBRA_PC_PREFIX_FROM_PCFILEDIR /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" ANTUMBRA_PC_PREFIX_FROM_PCFILEDIR "${ANTUMBRA_PC_PREFIX_FROM_PCFILEDIR}")
configure_file(cmake/antumbra.pc.in ${PROJECT_BINARY_DIR}/antumbra.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/antumbra.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
