expect: {robots: {Jay: {}}}
