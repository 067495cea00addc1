frazil_add_test(NAME test_io_vtk LABEL unit SOURCES test_vtk.cpp LIBS frazil_io frazil_mesh)
frazil_add_test(NAME test_io_checkpoint LABEL unit SOURCES test_checkpoint_file.cpp LIBS frazil_io)
frazil_add_test(NAME test_io_vtk_reader LABEL unit SOURCES test_vtk_reader.cpp
                LIBS frazil_io frazil_mesh)
