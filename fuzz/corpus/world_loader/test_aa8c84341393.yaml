expect: {robots: {Jay: true}}
