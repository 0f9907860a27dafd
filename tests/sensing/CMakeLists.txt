# tests for sensing/ (being written)
