# survplan_library(NAME SOURCES ... [PUBLIC ...] [PRIVATE ...]): the library survplan::NAME (file survplan_NAME),
# with its folder's include/ as its public headers, the project's warnings, installed and exported with the package.
function(survplan_library name)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target survplan_${name})
  add_library(${target} ${arg_SOURCES})
  add_library(survplan::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE} $<BUILD_INTERFACE:survplan_warnings>)
  install(TARGETS ${target} EXPORT survplanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# survplan_floor_options(TARGET): what the floors below the methods (system, model, geodesy, formats, field) compile
# with. sqrt never needs errno and nothing reads the floating-point exception flags: without them the compiler can
# vectorise the profile's sample loops and their selects. No contraction into FMA, which the profile's AVX-512 loops
# could use: every instruction set must give the baseline's bits.
function(survplan_floor_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
endfunction()
