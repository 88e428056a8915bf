# One GoogleTest executable per library folder (tests/<folder>/), discovered by CTest.
include(GoogleTest)

# boresight_add_test(NAME name SOURCES a.cc b.cc LIBS lib...)
function(boresight_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  # Tests include their helpers by path from the top ("tests/calib/calib_test_util.h").
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}
                             ${PROJECT_BINARY_DIR}/generated)
  target_compile_definitions(${T_NAME} PRIVATE
    BORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BORESIGHT_BINARY="$<TARGET_FILE:boresight>")
  # Ceres brings glog's definitions, which its precompiled header must see the same.
  boresight_links(links_ceres Ceres::ceres ${T_LIBS})
  if(links_ceres)
    boresight_precompile_headers(${T_NAME} test_ceres)
  else()
    boresight_precompile_headers(${T_NAME} test)
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "GLOG_minloglevel=1")
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
