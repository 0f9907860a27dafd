expect: {robots: {Jay: {min_replans: -1}}}
