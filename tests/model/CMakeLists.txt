# Geometry (meshes, mass properties, lattice fill) and model building (Bishop, rocks).
set(SPHDEM_MODEL_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
sphdem_add_test(NAME sphdem_geometry_tests
  SOURCES main.cpp mesh_tests.cpp rock_library_tests.cpp bishop_tests.cpp
  LABELS unit)
target_compile_definitions(sphdem_geometry_tests PRIVATE SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")

if(TARGET sphdem::vtk)
  sphdem_add_test(NAME sphdem_mesh_io_tests
    SOURCES main.cpp mesh_io_tests.cpp
    LINK sphdem::vtk
    LABELS unit)
  target_compile_definitions(sphdem_mesh_io_tests PRIVATE SPHDEM_DATA_DIR="${SPHDEM_MODEL_DATA_DIR}")
endif()
