# The view's key and gesture table against the style, the help and the README.
quatview_add_gtest(test_key_bindings
  SOURCES test_key_bindings.cpp
  LIBS quatview_interactors
  LABELS unit interactors
  RENDERS)
