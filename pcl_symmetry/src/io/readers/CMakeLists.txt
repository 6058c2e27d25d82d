# readers (helper-owned)
