ground:
  cell_size: 2.0
