# Run budget through a sweep (issue 17 item 2): the point cycles = 10000 (6e6 s simulated)
# is refused on --max-events
name: s
base: ../cds_original.yaml
parameter: cycles
values: [1, 10000]
