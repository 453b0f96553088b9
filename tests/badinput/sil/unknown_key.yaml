duration: 2
durashun: 3
