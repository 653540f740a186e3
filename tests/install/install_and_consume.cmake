# Installs the build into a scratch prefix, builds a consumer with find_package(antumbra
# CONFIG) against it, runs it, and checks the pkg-config file and the installed plugins.
set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed")
endif()
foreach(f include/antumbra/antumbra.h include/antumbra/plugin.h lib/libantumbra.so lib/antumbra/plugins/none.so
        lib/cmake/antumbra/antumbraConfig.cmake lib/pkgconfig/antumbra.pc)
    if(NOT EXISTS ${prefix}/${f})
        message(FATAL_ERROR "not installed: ${f}")
    endif()
endforeach()
file(GLOB test_plugins ${prefix}/lib/antumbra/plugins/broken_* ${prefix}/lib/antumbra/plugins/probe*)
if(test_plugins)
    message(FATAL_ERROR "test-only plugins were installed: ${test_plugins}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/consumer -G Ninja -DCMAKE_PREFIX_PATH=${prefix}
                        # a sanitizer build's library needs the consumer linked with its runtimes
                        "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINK_FLAGS}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring the consumer failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building the consumer failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib ${WORK}/consumer/consumer
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the consumer did not find the installed plugins:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${prefix}/lib/pkgconfig pkg-config --cflags --libs antumbra
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "-lantumbra")
    message(FATAL_ERROR "pkg-config antumbra failed: ${out}")
endif()
# Relocatable: the paths it gives lie under the --prefix the install was made with.
file(REAL_PATH "${prefix}" real_prefix)
foreach(var IN ITEMS libdir includedir plugindir)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${prefix}/lib/pkgconfig
                            pkg-config --variable=${var} antumbra
                    RESULT_VARIABLE rc OUTPUT_VARIABLE dir OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT rc EQUAL 0 OR dir STREQUAL "")
        message(FATAL_ERROR "pkg-config --variable=${var} antumbra failed")
    endif()
    file(REAL_PATH "${dir}" real)
    if(NOT real MATCHES "^${real_prefix}/" OR NOT IS_DIRECTORY "${real}")
        message(FATAL_ERROR "antumbra.pc's ${var} points outside the install prefix ${prefix}: ${dir}")
    endif()
endforeach()
