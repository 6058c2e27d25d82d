# Scorer (helper-owned)
