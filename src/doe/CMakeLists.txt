# The DOE library: factors, designs, models, analysis, inverse design and optimisation (no simulator).
bfsi_add_library(doe
  SOURCES factor.cpp text_table.cpp design.cpp factorial.cpp orthogonal_array.cpp response_surface_design.cpp
          space_filling.cpp design_builder.cpp model.cpp regression.cpp
          effects.cpp signal_to_noise.cpp model_selection.cpp general_linear_model.cpp analysis.cpp
          surrogate.cpp inverse_design.cpp optimizer.cpp
          distribution.cpp sobol_indices.cpp morris.cpp polynomial_sobol.cpp uncertainty.cpp sensitivity_design.cpp sensitivity_analysis.cpp
  DEPS bfsi_io Boost::boost NLopt::nlopt)
