# Runs the conformance suite on a test-only broken plugin and passes only when the suite
# fails (non-zero exit) and its output names the breach (regular expression EXPECT).
execute_process(COMMAND ${EXE} ${PLUGIN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
# Catch wraps long lines at 80 columns, where depends on the path of the build tree: match
# the text with every run of white space as one space.
string(REGEX REPLACE "[ \t\r\n]+" " " flat "${all}")
if(rc EQUAL 0)
    message(FATAL_ERROR "the conformance suite passed a plugin that breaks the rules:\n${all}")
endif()
if(NOT flat MATCHES "${EXPECT}")
    message(FATAL_ERROR "the suite failed, but not with /${EXPECT}/:\n${all}")
endif()
message(STATUS "the suite failed as expected (/${EXPECT}/)")
