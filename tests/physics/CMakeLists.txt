# tests for physics/ (being written)
