expect: {robots: {Jay: {max_idle_time: "2"}}}
