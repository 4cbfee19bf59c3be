# coupled: two-way coupled full-order runs (CFD + vehicle models), snapshot datasets, campaigns.
overtake_module(coupled
  SOURCES
    src/calibrate.cpp
    src/campaign.cpp
    src/compare.cpp
    src/checkpoint.cpp
    src/command.cpp
    src/coupled_run.cpp
    src/plan_view_flow.cpp
  DEPENDS base io vehicle vehicle_io cfd exchange)
