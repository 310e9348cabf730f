x 1;
label "never
closed;
