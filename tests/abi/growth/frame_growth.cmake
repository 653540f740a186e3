# cmake -DNORMAL=exe -DFUTURE=exe -DPLUGINS=dir -DOUT=dir -P frame_growth.cmake
# Runs the host built against today's antumbra_frame_desc and the one built against a
# grown one on the same plugin files; their masks and statistics must be identical.
file(MAKE_DIRECTORY ${OUT})
foreach(kind NORMAL FUTURE)
    execute_process(COMMAND ${${kind}} ${PLUGINS} ${OUT}/${kind}.bin RESULT_VARIABLE rc OUTPUT_VARIABLE log
                    ERROR_VARIABLE err)
    message("${kind}: ${log}${err}")
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${kind} host failed (${rc})")
    endif()
    string(REGEX MATCH "sizeof\\(antumbra_frame_desc\\) = ([0-9]+)" _ "${log}")
    set(size_${kind} ${CMAKE_MATCH_1})
endforeach()
if(NOT size_FUTURE GREATER size_NORMAL)
    message(FATAL_ERROR "the future host's antumbra_frame_desc (${size_FUTURE}) is not larger than today's (${size_NORMAL})")
endif()
file(SHA256 ${OUT}/NORMAL.bin a)
file(SHA256 ${OUT}/FUTURE.bin b)
if(NOT a STREQUAL b)
    message(FATAL_ERROR "masks differ between a host with a ${size_NORMAL}-byte and a ${size_FUTURE}-byte antumbra_frame_desc")
endif()
message("identical masks with antumbra_frame_desc of ${size_NORMAL} and ${size_FUTURE} bytes")
