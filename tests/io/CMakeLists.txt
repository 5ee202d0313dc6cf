if(TARGET sphdem::io)
  sphdem_add_test(NAME sphdem_io_tests
    SOURCES io_tests.cpp
    LINK sphdem::io $<TARGET_NAME_IF_EXISTS:sphdem::vtk>
    LABELS unit)
endif()
