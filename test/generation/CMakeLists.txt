# Generator tests (helper-owned)
