# Geometry (meshes, mass properties, lattice fill) and model building (Bishop, rocks).
# SPHDEM_DATA_DIR points the tests at the carried rock library (data/rocks).
set(SPHDEM_MODEL_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
sphdem_add_test(NAME sphdem_model_tests
  SOURCES mesh_tests.cpp rock_library_tests.cpp bishop_tests.cpp model_tests.cpp terrain_tests.cpp
  LABELS unit
  NO_UNITY)  # the files share helper names (rel_err) and detail namespaces
target_compile_definitions(sphdem_model_tests PRIVATE SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")

# The landslide scene builders (terrain slide, footings) on planar rasters.
sphdem_add_test(NAME sphdem_model_terrain_slide_tests
  SOURCES terrain_slide_tests.cpp
  LABELS unit)

sphdem_add_test(NAME sphdem_model_verification
  SOURCES verification_tests.cpp
  LABELS verification)
target_compile_definitions(sphdem_model_verification PRIVATE SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")

if(TARGET sphdem::vtk)
  sphdem_add_test(NAME sphdem_mesh_io_tests
    SOURCES mesh_io_tests.cpp
    LINK sphdem::vtk
    LABELS unit)
  target_compile_definitions(sphdem_mesh_io_tests PRIVATE SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")
endif()

# GeoTIFF reading through GDAL (Debian libgdal-dev): the terrain tests then also check GDAL.
find_package(GDAL QUIET)
if(GDAL_FOUND)
  sphdem_add_test(NAME sphdem_terrain_gdal_tests
    SOURCES terrain_tests.cpp
    LINK GDAL::GDAL
    LABELS unit)
  target_compile_definitions(sphdem_terrain_gdal_tests PRIVATE SPHDEM_HAVE_GDAL=1
    SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")
endif()

# Every geometry/ and model/ header compiles on its own and twice in one TU (build = test).
set(_inc ${PROJECT_SOURCE_DIR}/include)
file(GLOB _model_headers RELATIVE ${_inc} CONFIGURE_DEPENDS
  ${_inc}/sphdem/geometry/*.hpp ${_inc}/sphdem/model/*.hpp)
set(_plain "")
set(_vtk "")
foreach(h IN LISTS _model_headers)
  string(MAKE_C_IDENTIFIER "${h}" id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/self_contained/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${h}>\n#include <${h}>\n")
  if(h STREQUAL "sphdem/geometry/mesh_io.hpp")
    list(APPEND _vtk ${tu})
  else()
    list(APPEND _plain ${tu})
  endif()
endforeach()
sphdem_add_header_check(sphdem_model_headers_self_contained "${_plain}")
if(TARGET sphdem::vtk)
  sphdem_add_header_check(sphdem_model_headers_self_contained_vtk "${_vtk}" sphdem::vtk)
endif()
