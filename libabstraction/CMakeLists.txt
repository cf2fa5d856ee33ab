# The continuous side (polar abstraction, interface layer, simulation) lands here.
