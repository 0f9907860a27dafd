# tests for sim/ (being written)
