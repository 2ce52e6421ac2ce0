robots: {count: 3
  radius: [1, 2
