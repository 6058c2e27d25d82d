# Scorer tests (helper-owned)
