cmake_minimum_required(VERSION 3.25)
project(shadelab VERSION 0.1.0 DESCRIPTION "A CPU renderer for the classic lighting and shading models" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SHADELAB_BUILD_TESTS "Build the test suite" ON)
option(SHADELAB_BUILD_BENCH "Build the benchmarks" ON)
option(SHADELAB_WITH_EMBREE "Use Embree (libembree-dev) as the ray back ends' default accelerator where it is installed" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Every dependency comes from a Debian package (scripts/setup.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(tinyexr CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(hwy CONFIG REQUIRED)  # Highway: the SIMD shading core, dispatched at run time
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # the PNG encoder's compressor
# Optional: without it the ray back ends use the project's own BVH only (`--accel bvh`).
set(SHADELAB_HAVE_EMBREE OFF)
if(SHADELAB_WITH_EMBREE)
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    set(SHADELAB_HAVE_EMBREE ON)
  else()
    message(STATUS "Embree not found (libembree-dev): the ray back ends use the project's own BVH only")
  endif()
endif()

include(cmake/ShadelabModule.cmake)

# The layers stack core <- image <- scene <- shading <- raster <- render <- cli (see DESIGN.md).
shadelab_module(core    PUBLIC_DEPS glm::glm Threads::Threads)
shadelab_module(image   PUBLIC_DEPS shadelab_core PRIVATE_DEPS PkgConfig::STB PkgConfig::DEFLATE tinyexr::tinyexr)
shadelab_module(scene   PUBLIC_DEPS shadelab_core shadelab_image
                        PRIVATE_DEPS nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader fmt::fmt
                                     TinyGLTF::TinyGLTF assimp::assimp)
shadelab_module(shading PUBLIC_DEPS shadelab_core shadelab_scene shadelab_image PRIVATE_DEPS fmt::fmt hwy::hwy)
shadelab_module(raster  PUBLIC_DEPS shadelab_core shadelab_scene shadelab_shading)
shadelab_module(ray     PUBLIC_DEPS shadelab_core shadelab_scene shadelab_shading)
if(SHADELAB_HAVE_EMBREE)
  target_link_libraries(shadelab_ray PRIVATE embree)
  target_compile_definitions(shadelab_ray PRIVATE SHADELAB_HAVE_EMBREE)
endif()
shadelab_module(render  PUBLIC_DEPS shadelab_core shadelab_image shadelab_scene shadelab_raster shadelab_ray)
shadelab_module(tools   PUBLIC_DEPS shadelab_render PRIVATE_DEPS PkgConfig::STB fmt::fmt)

# The whole library as one target, for users of the installed package.
add_library(shadelab INTERFACE)
add_library(shadelab::shadelab ALIAS shadelab)
target_link_libraries(shadelab INTERFACE shadelab_core shadelab_image shadelab_scene shadelab_shading
                                         shadelab_raster shadelab_ray shadelab_render shadelab_tools)

add_executable(shadelab_cli src/cli/main.cpp src/cli/commands.cpp src/cli/explain_command.cpp)
set_target_properties(shadelab_cli PROPERTIES OUTPUT_NAME shadelab)
target_include_directories(shadelab_cli PRIVATE src)
target_link_libraries(shadelab_cli PRIVATE shadelab CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(shadelab_cli PRIVATE SHADELAB_VERSION="${PROJECT_VERSION}")
shadelab_warnings(shadelab_cli)

if(SHADELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHADELAB_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

include(cmake/ShadelabInstall.cmake)

# A user's own shaders in the pipeline (the README's example, kept compiling).
add_executable(lecture_shader examples/lecture_shader.cpp)
set_target_properties(lecture_shader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
target_link_libraries(lecture_shader PRIVATE shadelab CLI11::CLI11)
shadelab_warnings(lecture_shader)
