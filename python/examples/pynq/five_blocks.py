# A PYNQ 2.4 script in the style of the authors' mgm_overlay_test_image.py: the two remaps rectify a
# raw ELP camera pair (the frames of the board's capture 52fe7f8) through the ELP maps, then five SGM blocks compute the disparity with the driver's section
# arithmetic, polling ap_done. It runs unchanged on the board and on the platform:
#
#     python/examples/pynq/make_board_root.sh ../shared board
#     PYTHONPATH=build/python python3 -m stereo_vp.pynq --board-root board --out out/pynq --profile board \
#         --report out/pynq/report.json python/examples/pynq/five_blocks.py
from pynq import Overlay
from pynq import Xlnk
import numpy as np
import cv2
import time

IMG_WIDTH = 640
IMG_HEIGHT = 480
FILTER_SIZE = 9
FILTER_OFFS = int(FILTER_SIZE / 2)
SECTIONS = 5
SECTION_HEIGHT = int((IMG_HEIGHT - 2 * FILTER_OFFS) / SECTIONS)
ADDRESS_OFFSET = SECTION_HEIGHT * IMG_WIDTH
image_size = IMG_WIDTH * IMG_HEIGHT

overlay = Overlay('/home/xilinx/sgm_pynq_ver/census_mgm_multi_bit/design_1.bit')
print(list(overlay.ip_dict.keys()))
sgms = [getattr(overlay, 'SGM_GreyCost_%d' % k) for k in range(SECTIONS)]
remaps = [overlay.remap_hls_0, overlay.remap_hls_1]
inL_offs = sgms[0].register_map.inL.address
inR_offs = sgms[0].register_map.inR.address
outD_offs = sgms[0].register_map.outD.address
map_data_V = remaps[0].register_map.map_data_V.address
pin_V = remaps[0].register_map.pin_V.address
pout_V = remaps[0].register_map.pout_V.address

imagel = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/elp_left.png', 0)
imager = cv2.imread('/home/xilinx/sgm_pynq_ver/test_images/elp_right.png', 0)
left_rmap = np.fromfile("/home/xilinx/sgm_pynq_ver/elp_capture/elp640_left_rmap.bin", dtype=np.ubyte)
right_rmap = np.fromfile("/home/xilinx/sgm_pynq_ver/elp_capture/elp640_right_rmap.bin", dtype=np.ubyte)

xlnk = Xlnk()
Image_buf = xlnk.cma_alloc(0x0A00000, data_type="unsigned char")
phys = xlnk.cma_get_phy_addr(Image_buf)
buf = np.frombuffer(xlnk.cma_get_buffer(Image_buf, 13 * image_size), dtype=np.uint8)
buf[0:image_size] = imagel.flatten()                       # left raw image
buf[image_size:2 * image_size] = imager.flatten()          # right raw image
buf[2 * image_size:6 * image_size] = left_rmap             # left rectification map
buf[6 * image_size:10 * image_size] = right_rmap           # right rectification map

for k, r in enumerate(remaps):
    r.write(map_data_V, phys + (2 + 4 * k) * image_size)
    r.write(pin_V, phys + k * image_size)
    r.write(pout_V, phys + (10 + k) * image_size)
for k, b in enumerate(sgms):
    b.write(inL_offs, phys + 10 * image_size + k * ADDRESS_OFFSET)
    b.write(inR_offs, phys + 11 * image_size + k * ADDRESS_OFFSET)
    b.write(outD_offs, phys + 12 * image_size + k * ADDRESS_OFFSET)

start_time = time.time()
for r in remaps:
    r.register_map.CTRL.AP_START = 1
# (ap_done is clear-on-read: `while not (r0.AP_DONE and r1.AP_DONE)` would consume r0's and wait for ever)
rdone = [False, False]
while not all(rdone):
    for k, r in enumerate(remaps):
        rdone[k] = rdone[k] or r.register_map.CTRL.AP_DONE
print("remaps --- %s seconds ---" % (time.time() - start_time))
for b in sgms:
    b.register_map.CTRL.AP_START = 1
done = [False] * SECTIONS
while not all(done):
    for k, b in enumerate(sgms):
        done[k] = done[k] or b.register_map.CTRL.AP_DONE
print("remaps + SGM --- %s seconds ---" % (time.time() - start_time))

disp_im_buffer = buf[12 * image_size:13 * image_size].reshape(IMG_HEIGHT, IMG_WIDTH).copy()
cv2.imwrite('/home/xilinx/sgm_pynq_ver/output_images/disp_im_buffer.png', disp_im_buffer)
cv2.imwrite('/home/xilinx/sgm_pynq_ver/output_images/rec_iml_buffer.png',
            buf[10 * image_size:11 * image_size].reshape(IMG_HEIGHT, IMG_WIDTH))
print(xlnk.cma_stats())
xlnk.cma_free(Image_buf)
