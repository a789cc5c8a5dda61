// Replaced by the analysis code (issue 7).
