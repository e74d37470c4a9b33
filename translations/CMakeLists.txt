# translations: see docs/ARCHITECTURE.md
