# Scene generators (helper-owned)
