# wave_propagator: stage one, the multi-layer non-hydrostatic wave model.
# Library hycoast_propagator = the solver (src/*.cpp) + incident signals and
# wave analysis (src/waves/*.cpp); tools/*.cpp each become an executable.
file(GLOB HYCOAST_PROPAGATOR_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/waves/*.cpp)
add_library(hycoast_propagator STATIC ${HYCOAST_PROPAGATOR_SOURCES})
target_include_directories(hycoast_propagator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hycoast_propagator PUBLIC hycoast_format Eigen3::Eigen)

file(GLOB HYCOAST_PROPAGATOR_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
foreach(tool_source ${HYCOAST_PROPAGATOR_TOOLS})
  get_filename_component(tool ${tool_source} NAME_WE)
  add_executable(${tool} ${tool_source})
  target_link_libraries(${tool} PRIVATE hycoast_propagator)
endforeach()

# The block-tridiagonal pressure solve is dense K x K arithmetic: vector
# instructions (AVX2/AVX-512) make it several times faster. The project is built
# from source where it runs, so tune the solver library for the build machine
# unless asked not to (-DHYCOAST_NATIVE=OFF for a portable binary).
option(HYCOAST_NATIVE "Tune the propagator library for the build machine (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native HYCOAST_HAVE_MARCH_NATIVE)
if(HYCOAST_NATIVE AND HYCOAST_HAVE_MARCH_NATIVE)
  target_compile_options(hycoast_propagator PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-march=native>)
endif()
# sqrt and cbrt of the physics need not set errno: lets them compile to single instructions.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hycoast_propagator PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>)
endif()
