bfsi_add_library(report
  SOURCES plot.cpp
  DEPS bfsi_io PkgConfig::PLPLOT)
