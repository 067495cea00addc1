add_library(frazil_io
  base64.cpp
  atomic_file.cpp
  vtk_xml.cpp
  vtk_unstructured.cpp
  vtk_polydata.cpp
  pvd_collection.cpp
  xml_tags.cpp
  vtk_reader.cpp
  pvd_reader.cpp
  checkpoint_crc32.cpp
  checkpoint_file.cpp
  checkpoint_folder.cpp
)
target_link_libraries(frazil_io PUBLIC frazil_core frazil_mesh PRIVATE frazil_options)
if(FRAZIL_BUILD_FUZZ)  # coverage instrumentation for libFuzzer (tests/fuzz)
  target_compile_options(frazil_io PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endif()
