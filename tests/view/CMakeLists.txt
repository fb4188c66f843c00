hatch_test(view_test INTERNALS
  SOURCES camera_test.cpp depth_buffer_test.cpp edge_map_test.cpp outline_test.cpp shading_test.cpp
  LIBS hatch_view)
