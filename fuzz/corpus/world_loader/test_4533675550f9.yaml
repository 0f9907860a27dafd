expect: {robots: {Jay: {reaches_goal: maybe}}}
