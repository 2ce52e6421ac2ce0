robots: {count: 6, radius: 0.2}
initial: {size: [12.0, 12.0], speed_max: 1.0, min_separation: 1.0}
reference: {velocity: [1.0, 0.0]}
regions:
  - {start: 0.0, shape: circle, radius: 3.0}
simulation: {duration: 5.0}
description: &a [x, x, x, x, x, x, x, x, x]
b1: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
b2: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
b3: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
b4: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
b5: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
b6: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
b7: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
b8: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
