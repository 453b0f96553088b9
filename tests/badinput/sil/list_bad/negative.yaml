description: a line
duration: -1
