cmake_minimum_required(VERSION 3.22)
project(hycoast VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Options
option(HYCOAST_CPU_ONLY "Do not build the CUDA backend even if nvcc is found" OFF)
option(HYCOAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYCOAST_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HYCOAST_BUILD_BENCH "Build the benchmarks under bench/" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# CUDA is enabled only when a compiler is present (the GPU backend is optional).
set(HYCOAST_HAVE_CUDA OFF)
if(NOT HYCOAST_CPU_ONLY)
  include(CheckLanguage)
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    enable_language(CUDA)
    set(CMAKE_CUDA_STANDARD 17)
    set(CMAKE_CUDA_STANDARD_REQUIRED ON)
    set(HYCOAST_HAVE_CUDA ON)
  endif()
endif()
message(STATUS "hycoast: CUDA backend ${HYCOAST_HAVE_CUDA}")

if(HYCOAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# Dependencies (all from Debian packages; scripts/install-deps.sh installs them)
find_package(netCDF REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF_CXX4 REQUIRED IMPORTED_TARGET netcdf-cxx4)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Debian's interpreter sees Debian's numpy/netCDF4/xarray; a pyenv python3 first on PATH does not.
set(HYCOAST_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter with numpy, scipy, netCDF4, xarray")

# Version and git revision, recorded in every output file's `source` attribute.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE HYCOAST_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT HYCOAST_GIT_REVISION)
  set(HYCOAST_GIT_REVISION "unknown")
endif()

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

if(HYCOAST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(interface_format)
add_subdirectory(wave_propagator)
add_subdirectory(sph_nearshore)
if(HYCOAST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HYCOAST_BUILD_BENCH)
  add_subdirectory(bench)
endif()
