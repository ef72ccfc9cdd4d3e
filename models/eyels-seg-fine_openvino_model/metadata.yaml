description: Ultralytics eyels-seg-p model trained on datasets/seg-crop320/data.yaml
author: Ultralytics
date: '2026-12-24T11:57:24.348975+00:00'
version: 8.4.190
license: AGPL-3.0 License (https://ultralytics.com/license)
docs: https://docs.ultralytics.com
stride: 32
task: segment
head: Segment
batch: 1
imgsz:
- 320
- 320
names:
  0: needle
  1: needle_shadow
args:
  data: null
  batch: 1
  fraction: 1.0
  quantize: null
  nms: null
  dynamic: false
channels: 3
end2end: false
