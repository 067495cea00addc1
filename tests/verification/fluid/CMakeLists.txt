frazil_add_test(NAME test_fluid_verification LABEL verification
  SOURCES test_poiseuille.cpp test_cavity.cpp test_kovasznay.cpp test_taylor_green.cpp
          test_porous_block.cpp test_square_duct.cpp
  LIBS frazil_fluid frazil_render)
frazil_add_test(NAME test_fluid_kovasznay_mls LABEL verification
  SOURCES test_kovasznay_mls.cpp
  LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_manufactured_3d LABEL verification
  SOURCES test_manufactured_3d.cpp
  LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_porous_jump LABEL verification
  SOURCES test_porous_jump.cpp
  LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_amg_pressure LABEL verification
  SOURCES test_amg_pressure.cpp ${CMAKE_SOURCE_DIR}/tests/common/mpi_sanitizer_options.cpp
  LIBS frazil_fluid frazil_render)
frazil_add_test(NAME test_fluid_porous_jump_zones LABEL verification
  SOURCES test_porous_jump_zones.cpp
  LIBS frazil_fluid)
frazil_add_test(NAME test_fluid_valve LABEL verification
  SOURCES test_valve.cpp
  LIBS frazil_fluid)
