koppla_add_library(hmf
  SOURCES Expression.cpp ModelFile.cpp Results.cpp Validation.cpp
  DEPENDS koppla::tlm
  PRIVATE_DEPENDS pugixml::pugixml)

if(KOPPLA_BUILD_TESTS)
  file(GLOB KOPPLA_HMF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  koppla_add_test(koppla_hmf_tests
    SOURCES ${KOPPLA_HMF_TEST_SOURCES}
    DEPENDS koppla::hmf koppla_test_support)
endif()
