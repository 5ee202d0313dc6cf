# Smoke tests of the example drivers: each runs at a tiny resolution for a
# short simulated time; the check is that outputs exist and are finite.
if(TARGET sphdem::io AND SPHDEM_BUILD_EXAMPLES)
  add_executable(sphdem_check_outputs check_outputs.cpp)
  target_link_libraries(sphdem_check_outputs PRIVATE nlohmann_json::nlohmann_json sphdem_project_options)
endif()
