robots:
	count: 3
