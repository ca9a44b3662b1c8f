"""Versioned artifacts: deterministic YAML, JSON Schemas, hashing, atomic writes."""
