# The commands README.md and docs/*.md show, run against the build's executable, and the
# links of the Markdown pages, resolved inside the repository. One test per page: the
# pages are listed when ctest runs (PRE_TEST), so a page added later is tested without
# relinking test_docs.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
boresight_add_test(NAME test_docs SOURCES doc_commands.cc doc_commands_test.cc doc_links_test.cc
                   ../apps/app_test_util.cc)
add_dependencies(test_docs boresight)
# GCC 12's <regex> trips -Wmaybe-uninitialized inside std::function in the sanitizers'
# build (a false positive in libstdc++'s regex automaton state, _StateT); these tests'
# patterns are constants. The warning stays on everywhere else.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(test_docs PRIVATE -Wno-maybe-uninitialized)
endif()
