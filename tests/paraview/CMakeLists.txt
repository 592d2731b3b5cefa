# The ParaView hand-off (data/ParaViewExport.h, docs/scaling.md): the
# generated pvbatch script against quatview's cameras and silhouettes. The
# pvbatch tests skip without ParaView (scripts/setup-paraview.sh installs it);
# QUATVIEW_REQUIRE_PARAVIEW=1 makes that a failure.
quatview_add_gtest(test_paraview_export
  SOURCES test_paraview_export.cpp
  LIBS quatview_data VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage
       nlohmann_json::nlohmann_json
  LABELS paraview
  DISPLAY)
vtk_module_autoinit(TARGETS test_paraview_export MODULES VTK::RenderingOpenGL2)
