# A downstream project built against an installed sphdem (not part of the main build).
cmake_minimum_required(VERSION 3.21)
project(sphdem_downstream LANGUAGES CXX)
find_package(sphdem CONFIG REQUIRED COMPONENTS TBB)
add_executable(downstream_demo main.cpp)
target_link_libraries(downstream_demo PRIVATE sphdem::sphdem sphdem::tbb)
