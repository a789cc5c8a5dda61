// Replaced by the scenario loader (issue 2).
