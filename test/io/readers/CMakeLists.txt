# reader tests (helper-owned)
