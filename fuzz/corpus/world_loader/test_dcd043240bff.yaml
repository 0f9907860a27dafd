expect: {robots: {Jay: {max_replan: 3}}}
