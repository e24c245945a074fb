# roughcool::sim — event-driven simulator (issue 4). Depends on theory's collision rule only.
roughcool_add_library(sim
  SOURCES
    src/simulation.cpp
    src/snapshot.cpp
    src/run.cpp
  PUBLIC_LIBS roughcool::theory
  PRIVATE_LIBS fmt::fmt Threads::Threads)
