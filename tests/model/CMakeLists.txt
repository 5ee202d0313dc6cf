# Geometry (meshes, mass properties, lattice fill) and model building (Bishop, rocks).
# SPHDEM_DATA_DIR points the tests at the carried rock library (data/rocks).
set(SPHDEM_MODEL_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
sphdem_add_test(NAME sphdem_model_tests
  SOURCES main.cpp mesh_tests.cpp rock_library_tests.cpp bishop_tests.cpp model_tests.cpp terrain_tests.cpp
  LABELS unit)
target_compile_definitions(sphdem_model_tests PRIVATE SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")

sphdem_add_test(NAME sphdem_model_verification
  SOURCES main.cpp verification_tests.cpp
  LABELS verification)
target_compile_definitions(sphdem_model_verification PRIVATE SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")

if(TARGET sphdem::vtk)
  sphdem_add_test(NAME sphdem_mesh_io_tests
    SOURCES main.cpp mesh_io_tests.cpp
    LINK sphdem::vtk
    LABELS unit)
endif()

# GeoTIFF reading through GDAL (Debian libgdal-dev): the terrain tests then also check GDAL.
find_package(GDAL QUIET)
if(GDAL_FOUND)
  sphdem_add_test(NAME sphdem_terrain_gdal_tests
    SOURCES main.cpp terrain_tests.cpp
    LINK GDAL::GDAL
    LABELS unit)
  target_compile_definitions(sphdem_terrain_gdal_tests PRIVATE SPHDEM_HAVE_GDAL=1
    SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")
endif()
