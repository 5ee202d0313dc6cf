# Checkpoint/restart tests (label restart): each runs a driver uninterrupted, then again with a
# tiny checkpoint.interval_s, SIGKILLs it at a random moment after its first checkpoint, restarts
# it with --restart and requires the same summary.json (wall time left out) and byte-identical
# outputs (kill_restart.py). Coarse scenes, a few seconds each. The drivers are defined after
# tests/, so the tests are registered at the end of the top-level directory.
# The solvers' save/restore on Serial: stop, save, restore, continue == never stopped, bit for bit.
sphdem_add_test(NAME sphdem_restart_tests SOURCES checkpoint_tests.cpp LABELS restart)

if(NOT SPHDEM_BUILD_EXAMPLES OR SPHDEM_SANITIZE)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
set(SPHDEM_RESTART_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "restart tests")
set(SPHDEM_RESTART_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "restart tests")
cmake_language(EVAL CODE
  "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL include [[${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake]])")
