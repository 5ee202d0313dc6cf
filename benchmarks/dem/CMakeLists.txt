# DEM benchmarks (Google Benchmark): the soil-only solver against the coupled solver type with
# dem::NoContact (must cost the same: no DEM arrays, no DEM sweep), and a rock on the bed.
add_executable(sphdem_dem_bench dem_bench.cpp)
target_link_libraries(sphdem_dem_bench PRIVATE sphdem::sphdem benchmark::benchmark sphdem_project_options)
target_include_directories(sphdem_dem_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/dem)
