# roughcool::sim — event-driven simulator and DSMC of the homogeneous Boltzmann-Enskog equation.
# Depends on theory's collision rule only.
roughcool_add_library(sim
  SOURCES
    src/simulation.cpp
    src/engine.cpp
    src/engine_checkpoint.cpp
    src/snapshot.cpp
    src/snapshot_hdf5.cpp
    src/run.cpp
    src/dsmc.cpp
    src/protocol.cpp
  PUBLIC_LIBS roughcool::theory
  PRIVATE_LIBS fmt::fmt Threads::Threads HDF5::HDF5)
