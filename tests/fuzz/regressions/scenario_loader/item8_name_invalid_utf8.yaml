# Issue 17 item 8: validated, simulated, then died writing JSON
name: "badÿname"
