bfsi_add_library(core
  SOURCES log.cpp progress.cpp strings.cpp interrupt.cpp
  DEPS Eigen3::Eigen fmt::fmt spdlog::spdlog Threads::Threads)
