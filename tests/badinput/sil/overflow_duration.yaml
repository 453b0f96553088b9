duration: 1e999
