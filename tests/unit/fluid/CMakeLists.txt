frazil_add_test(NAME test_fluid_operators LABEL unit
  SOURCES test_gradient.cpp test_solver_basics.cpp
  LIBS frazil_fluid)
