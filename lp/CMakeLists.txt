# One wrapper over CLP's simplex (coinor-libclp-dev) for every linear program: refine's and the order bound's.
survplan_library(lp
  SOURCES src/linear_program.cpp
  PRIVATE ${CLP_LIBRARY} ${COINUTILS_LIBRARY})
target_include_directories(survplan_lp SYSTEM PRIVATE ${CLP_INCLUDE_DIR})
target_compile_features(survplan_lp PUBLIC cxx_std_20)
