# tests for control/ (being written)
