# find_package(antumbra CONFIG) and pkg-config work against an installed copy.
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DWORK=${PROJECT_BINARY_DIR}/install-test
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 "-DCONSUMER_LINK_FLAGS=$<$<BOOL:${ANTUMBRA_SANITIZE}>:-fsanitize=address,undefined>" -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
