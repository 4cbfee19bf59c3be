# exchange: the one loop through which the vehicle models and any aerodynamic model (the CFD, the
# ROM) trade loads and motion every exchange step.
overtake_module(exchange
  SOURCES
    src/exchange.cpp
  DEPENDS base vehicle)
