"""The semi-online stage: contract and skill agents fill skill schemas per object."""
