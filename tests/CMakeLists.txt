find_package(Catch2 REQUIRED)
include(Catch)
add_executable(amrtwin_tests
  test_main.cpp)
target_link_libraries(amrtwin_tests PRIVATE amrtwin_io Catch2::Catch2WithMain)
catch_discover_tests(amrtwin_tests)
