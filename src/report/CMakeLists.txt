bfsi_add_library(report
  SOURCES plot.cpp doe_charts.cpp run_report.cpp sensitivity_charts.cpp
  DEPS bfsi_io bfsi_doe PkgConfig::PLPLOT)
