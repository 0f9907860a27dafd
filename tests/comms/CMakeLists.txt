# tests for comms/ (being written)
