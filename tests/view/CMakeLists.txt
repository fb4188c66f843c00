hatch_test(view_test
  SOURCES camera_test.cpp depth_buffer_test.cpp outline_test.cpp shading_test.cpp
  LIBS hatch_view)
