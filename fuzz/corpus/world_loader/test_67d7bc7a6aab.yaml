expect: {robots: {Jay: {max_arrival_time: -2}}}
