expect: {robots: {[Jay]: {}}}
