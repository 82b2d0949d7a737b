format: steadymap-label-table
version: x
