message(STATUS "tests: none yet")
