# roughcool::compare — theory against simulation: Gaussian-breakdown diagnostics, reports, the derivation walk.
roughcool_add_library(compare
  SOURCES
    src/diagnostics.cpp
    src/analyze.cpp
    src/report.cpp
    src/derivation.cpp
  PUBLIC_LIBS roughcool::theory roughcool::sim
  PRIVATE_LIBS fmt::fmt)
