find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Small helpers shared by the tests: temporary folders, golden-image comparison, running the CLI.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(shadelab_test_support STATIC ${support_sources})
target_include_directories(shadelab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_test_support PUBLIC shadelab GTest::gtest fmt::fmt)
target_compile_definitions(shadelab_test_support PUBLIC
  SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHADELAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  SHADELAB_BINARY="$<TARGET_FILE:shadelab_cli>")

# One test program per module folder (tests mirror src/).
foreach(module core image scene shading raster ray render cli tools)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(test_sources)
    set(target shadelab_tests_${module})
    add_executable(${target} ${test_sources})
    target_link_libraries(${target} PRIVATE shadelab_test_support GTest::gtest_main)
    shadelab_warnings(${target})
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${module}." PROPERTIES TIMEOUT 300)
  endif()
endforeach()
if(TARGET shadelab_tests_image)
  # A second, independent PNG decoder checks the encoder's files (stb_image is the first).
  pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
  find_package(ZLIB REQUIRED)  # to read the encoder's IDAT stream back
  target_link_libraries(shadelab_tests_image PRIVATE PkgConfig::SPNG ZLIB::ZLIB)
endif()
if(TARGET shadelab_tests_cli)
  # The CLI tests run the real binaries: the shadelab command and the example programs.
  add_dependencies(shadelab_tests_cli shadelab_cli lecture_shader)
  target_compile_definitions(shadelab_tests_cli PRIVATE SHADELAB_LECTURE_SHADER="$<TARGET_FILE:lecture_shader>")
  target_link_libraries(shadelab_tests_cli PRIVATE nlohmann_json::nlohmann_json)  # `bench --json` is parsed
endif()

# Debian's assimp-testmodels corpus through the real binary, one process per file under `timeout`
# (skipped where the package is absent).
file(GLOB corpus_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*.cpp)
if(corpus_sources)
  add_executable(shadelab_tests_corpus ${corpus_sources})
  target_link_libraries(shadelab_tests_corpus PRIVATE shadelab_test_support GTest::gtest_main)
  shadelab_warnings(shadelab_tests_corpus)
  add_dependencies(shadelab_tests_corpus shadelab_cli)
  gtest_discover_tests(shadelab_tests_corpus DISCOVERY_TIMEOUT 60 TEST_PREFIX "corpus." PROPERTIES TIMEOUT 900)
endif()

# The gl model against Mesa's OpenGL itself, where OSMesa is installed (scripts/setup.sh installs it).
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  file(GLOB gl_reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl_reference/*.cpp)
  if(gl_reference_sources)
    add_executable(shadelab_tests_gl_reference ${gl_reference_sources})
    target_link_libraries(shadelab_tests_gl_reference PRIVATE shadelab_test_support GTest::gtest_main PkgConfig::OSMESA)
    shadelab_warnings(shadelab_tests_gl_reference)
    gtest_discover_tests(shadelab_tests_gl_reference DISCOVERY_TIMEOUT 60 TEST_PREFIX "gl_reference." PROPERTIES TIMEOUT 300)
  endif()
else()
  message(STATUS "OSMesa not found: the OpenGL reference tests are not built")
endif()

# The installed package works for another project: find_package(shadelab) and shadelab::shadelab.
# (Not in a sanitizer build: the consumer, built plainly, could not link the instrumented libraries.)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME install.find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(install.find_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The README's user-shader example runs and writes its picture.
add_test(NAME examples.lecture_shader COMMAND lecture_shader ${CMAKE_CURRENT_BINARY_DIR}/output/lecture_shader.png)

# DESIGN.md's one-way module graph, read from every #include of src/ and include/shadelab/; the second
# test runs the same check on a fixture tree with one crossing (ray including raster), which it must name.
add_test(NAME design.ModuleBoundariesHold
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake)
add_test(NAME design.ModuleBoundariesCatchACrossing
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/module_boundaries
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake)
set_tests_properties(design.ModuleBoundariesCatchACrossing PROPERTIES
  PASS_REGULAR_EXPRESSION "src/ray/crosses.cpp:2: module ray includes shadelab/raster/bin.hpp"
  FAIL_REGULAR_EXPRESSION "allowed.hpp")

# The SIMD shading core's test forces each instruction set Highway compiled in turn.
if(TARGET shadelab_tests_shading)
  target_link_libraries(shadelab_tests_shading PRIVATE hwy::hwy)
endif()
