"""MultiON's learned baselines (NoMap, ProjNeuralMap) with shipped weights, run in numpy."""
