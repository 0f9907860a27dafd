expect: {robots: {Jay: {min_replans: 4, max_replans: 3}}}
