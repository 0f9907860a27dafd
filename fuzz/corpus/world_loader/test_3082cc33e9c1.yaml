expect: {robots: [Jay]}
