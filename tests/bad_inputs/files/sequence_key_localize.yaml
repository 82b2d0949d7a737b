localizer:
  {particles: 1}: 500
