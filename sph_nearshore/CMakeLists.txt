# sph_nearshore: stage two, the weakly compressible SPH solver (2D x-z).
# Library hycoast_sph = src/*.cpp (the coupling's moving_boundary*.cpp joins
# it through the glob); the executable is app/sph_nearshore.cpp. The physics
# lives in HOST_DEVICE headers under include/hycoast/sph/; where nvcc is
# present a CUDA translation unit (src/*.cu) compiles them for the device.
file(GLOB HYCOAST_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hycoast_sph STATIC ${HYCOAST_SPH_SOURCES})
target_include_directories(hycoast_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hycoast_sph PUBLIC hycoast_format OpenMP::OpenMP_CXX)

if(HYCOAST_HAVE_CUDA)
  file(GLOB HYCOAST_SPH_CUDA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cu)
  add_library(hycoast_sph_cuda STATIC ${HYCOAST_SPH_CUDA_SOURCES})
  target_include_directories(hycoast_sph_cuda PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  # -fmad=false: no fused multiply-add contraction in device code, as in the
  # x86-64 host code, so that the CUDA backend reproduces the CPU bit for bit
  # (tests/gpu); the interaction is bound by neighbour gathers, not by FMA rate.
  target_compile_options(hycoast_sph_cuda PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr> $<$<COMPILE_LANGUAGE:CUDA>:-fmad=false>)
  set_target_properties(hycoast_sph_cuda PROPERTIES CUDA_SEPARABLE_COMPILATION OFF)
  find_package(CUDAToolkit REQUIRED)
  target_link_libraries(hycoast_sph_cuda PUBLIC hycoast_format CUDA::cudart_static)
  # The CUDA step (backend "cuda") joins the solver; src/backend.cpp stubs it otherwise.
  target_compile_definitions(hycoast_sph PRIVATE HYCOAST_HAVE_CUDA=1)
  target_link_libraries(hycoast_sph PUBLIC hycoast_sph_cuda)
endif()

add_executable(sph_nearshore ${CMAKE_CURRENT_SOURCE_DIR}/app/sph_nearshore.cpp)
target_link_libraries(sph_nearshore PRIVATE hycoast_sph)
