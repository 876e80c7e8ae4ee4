# koppla::gmsh: Gmsh models (.geo, .msh) -> the mesh of an LS-DYNA deck (docs/gmsh.md). Gmsh's
# API is private to GmshReader.cpp; the converter works on the plain GmshMesh.
koppla_add_library(gmsh
  SOURCES GmshReader.cpp MeshConverter.cpp ElementShape.cpp
  DEPENDS koppla::core koppla::dyna
  PRIVATE_DEPENDS koppla_gmsh_api nlohmann_json::nlohmann_json)

if(KOPPLA_BUILD_TESTS)
  file(GLOB KOPPLA_GMSH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  koppla_add_test(koppla_gmsh_tests
    SOURCES ${KOPPLA_GMSH_TEST_SOURCES}
    DEPENDS koppla::gmsh koppla::dyna koppla::fe_output koppla_test_support
    TEST_PREFIX gmsh.)
endif()
