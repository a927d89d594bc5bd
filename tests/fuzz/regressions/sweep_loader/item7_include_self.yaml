# Issue 17 item 7: includes amplify (each file including the next four times); here the
# file includes itself four times: unbounded without a cap on depth and total
name: study
include: [input.yaml, input.yaml, input.yaml, input.yaml]
