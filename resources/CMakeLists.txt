# resources: see docs/ARCHITECTURE.md
